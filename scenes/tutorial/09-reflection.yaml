# Step 9: reflection. The sphere is a mirror: at its hits a reflected ray, R = D - 2 (D.N) N,
# is traced as the camera's were, and its colour weighed by the reflection coefficient.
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
  - {name: mirror, color: [0.9, 0.9, 0.95], ambient: 0.02, diffuse: 0.1, specular: 0.6, shininess: 100, reflection: 0.8}
  - {name: floor, texture: checks, ambient: 0.15, diffuse: 0.7}
  - {name: yellow, color: [0.95, 0.8, 0.2], ambient: 0.15, diffuse: 0.7, specular: 0.5, shininess: 40}
lights:
  - {position: [5, 6, 3], color: 0.8}
  - {position: [-4, 3, 6], color: 0.3}
shapes:
  - {type: sphere, center: [0, 0.8, 0], radius: 0.8, material: mirror}
  - {type: plane, normal: [0, 1, 0], offset: 0, material: floor}
  - type: polygon           # a pentagram drawn as one self-crossing outline
    points: [[-1.9, 1.7, -0.5], [-2.311, 0.434, -0.5], [-1.234, 1.216, -0.5], [-2.566, 1.216, -0.5], [-1.489, 0.434, -0.5]]
    material: yellow
  - type: polygon           # the same outline, inside by the sum of angles
    points: [[1.9, 1.7, -0.5], [1.489, 0.434, -0.5], [2.566, 1.216, -0.5], [1.234, 1.216, -0.5], [2.311, 0.434, -0.5]]
    polygon_test: angle_sum
    material: yellow
