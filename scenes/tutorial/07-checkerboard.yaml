# Step 7: the checkerboard: the floor's colour is a function of the hit point,
# floor(x / size) + floor(z / size) even or odd.
camera:
  from: [0, 1.6, 6]
  at: [0, 0.7, 0]
  fov: 40
  resolution: [200, 150]
background: [0.25, 0.45, 0.7]
ambient: 1
textures:
  - {name: checks, type: checker, even: 0.85, odd: 0.15, size: 0.5}
materials:
  - {name: red, color: [0.85, 0.15, 0.1], ambient: 0.15, diffuse: 0.7, specular: 0.5, shininess: 40}
  - {name: floor, texture: checks, ambient: 0.15, diffuse: 0.7}
  - {name: yellow, color: [0.95, 0.8, 0.2], ambient: 0.15, diffuse: 0.7, specular: 0.5, shininess: 40}
lights:
  - {position: [-2, 4, 8], color: 0.8}
  - {position: [3, 2, 7], color: 0.3}
shapes:
  - {type: sphere, center: [0, 0.8, 0], radius: 0.8, material: red}
  - {type: plane, normal: [0, 1, 0], offset: 0, material: floor}
  - type: polygon           # a pentagram drawn as one self-crossing outline
    points: [[-1.9, 1.7, -0.5], [-2.311, 0.434, -0.5], [-1.234, 1.216, -0.5], [-2.566, 1.216, -0.5], [-1.489, 0.434, -0.5]]
    material: yellow
  - type: polygon           # the same outline, inside by the sum of angles
    points: [[1.9, 1.7, -0.5], [1.489, 0.434, -0.5], [2.566, 1.216, -0.5], [1.234, 1.216, -0.5], [2.311, 0.434, -0.5]]
    polygon_test: angle_sum
    material: yellow
