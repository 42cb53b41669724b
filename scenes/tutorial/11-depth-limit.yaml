# Step 11: the depth limit. The scene of step 10 with max_depth 2: the eye ray and one more
# bounce; a ray at depth 2 is shaded locally and spawns nothing. Glass, which needs two
# refractions to be seen through, goes dark; the mirror still shows its first reflection.
camera:
  from: [0, 1.6, 6]
  at: [0, 0.7, 0]
  fov: 40
  resolution: [200, 150]
background: [0.25, 0.45, 0.7]
ambient: 1
render: {max_depth: 2}
textures:
  - {name: checks, type: checker, even: 0.85, odd: 0.15, size: 0.5}
materials:
  - {name: mirror, color: [0.9, 0.9, 0.95], ambient: 0.02, diffuse: 0.1, specular: 0.6, shininess: 100, reflection: 0.8}
  - {name: floor, texture: checks, ambient: 0.15, diffuse: 0.7}
  - {name: yellow, color: [0.95, 0.8, 0.2], ambient: 0.15, diffuse: 0.7, specular: 0.5, shininess: 40}
  - {name: glass, color: 1, ambient: 0, diffuse: 0.02, specular: 0.8, shininess: 200, transmission: 0.95, ior: 1.5, fresnel: true}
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
  - type: box               # a glass cube turned 45 degrees: total internal reflection
    min: [-0.45, 0, -0.45]
    max: [0.45, 0.9, 0.45]
    transform: [{rotate: {axis: [0, 1, 0], angle: 45}}, {translate: [1.1, 0, 1.8]}]
    material: glass
  - {type: sphere, center: [-1.0, 0.5, 2.2], radius: 0.5, material: glass}
