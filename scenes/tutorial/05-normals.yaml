# Step 5: the normal at the hit. Lit by one light at the eye, with only the diffuse term, each
# point is as bright as the cosine between its normal and the direction to the light (N.L).
camera:
  from: [0, 1.6, 6]
  at: [0, 0.7, 0]
  fov: 40
  resolution: [200, 150]
background: [0.25, 0.45, 0.7]
ambient: 1
materials:
  - {name: red, color: [0.85, 0.15, 0.1], ambient: 0, diffuse: 1}
  - {name: grey, color: 0.5, ambient: 0, diffuse: 1}
  - {name: yellow, color: [0.95, 0.8, 0.2], ambient: 0, diffuse: 1}
lights: [{position: [0, 1.6, 6]}]
shapes:
  - {type: sphere, center: [0, 0.8, 0], radius: 0.8, material: red}
  - {type: plane, normal: [0, 1, 0], offset: 0, material: grey}
  - type: polygon           # a pentagram drawn as one self-crossing outline
    points: [[-1.9, 1.7, -0.5], [-2.311, 0.434, -0.5], [-1.234, 1.216, -0.5], [-2.566, 1.216, -0.5], [-1.489, 0.434, -0.5]]
    material: yellow
  - type: polygon           # the same outline, inside by the sum of angles
    points: [[1.9, 1.7, -0.5], [1.489, 0.434, -0.5], [2.566, 1.216, -0.5], [1.234, 1.216, -0.5], [2.311, 0.434, -0.5]]
    polygon_test: angle_sum
    material: yellow
