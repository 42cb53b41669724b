# Step 4: polygons, by the plane of the polygon and then an inside test. Both stars are one
# self-crossing outline of five vertices: the left one takes the crossing test (its middle,
# crossed twice, is outside), the right one the lecture's angle sum (720 degrees: inside).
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
  - {name: yellow, color: [0.95, 0.8, 0.2], ambient: 1, diffuse: 0}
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
