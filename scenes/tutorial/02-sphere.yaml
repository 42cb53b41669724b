# Step 2: a sphere, found by solving the ray/sphere quadratic. Flat colour (ambient only): a
# pixel is red where the ray hits, background where it does not.
camera:
  from: [0, 1.6, 6]
  at: [0, 0.7, 0]
  fov: 40
  resolution: [200, 150]
background: [0.25, 0.45, 0.7]
ambient: 1
materials:
  - {name: red, color: [0.85, 0.15, 0.1], ambient: 1, diffuse: 0}
shapes:
  - {type: sphere, center: [0, 0.8, 0], radius: 0.8, material: red}
