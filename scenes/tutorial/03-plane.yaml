# Step 3: an infinite plane under the sphere, by ray/plane: t = -(N.o + D) / N.d.
camera:
  from: [0, 1.6, 6]
  at: [0, 0.7, 0]
  fov: 40
  resolution: [200, 150]
background: [0.25, 0.45, 0.7]
ambient: 1
materials:
  - {name: red, color: [0.85, 0.15, 0.1], ambient: 1, diffuse: 0}
  - {name: grey, color: 0.5, ambient: 1, diffuse: 0}
shapes:
  - {type: sphere, center: [0, 0.8, 0], radius: 0.8, material: red}
  - {type: plane, normal: [0, 1, 0], offset: 0, material: grey}
