# Keenan Crane's Spot (public domain, scenes/meshes/spot) with its image texture on
# the mesh's uvs, on a uv checkerboard floor.
camera:
  from: [2.2, 1.1, 2.6]
  at: [0, 0.15, 0]
  fov: 30
  resolution: [640, 480]
background: [0.55, 0.7, 0.85]
textures:
  - name: hide
    type: image
    file: ../meshes/spot/spot_texture.png
  - name: tiles
    type: checker
    mapping: uv
    size: 0.5
    even: [0.85, 0.85, 0.8]
    odd: [0.35, 0.4, 0.45]
materials:
  - name: cow
    texture: hide
    ambient: 0.2
    diffuse: 0.8
    specular: 0.1
    shininess: 30
  - name: floor
    texture: tiles
    ambient: 0.2
    diffuse: 0.8
lights:
  - position: [3, 5, 4]
    color: 0.9
  - position: [-4, 2, 1]
    color: 0.25
shapes:
  - type: plane
    normal: [0, 1, 0]
    point: [0, -0.74, 0]
    material: floor
  - type: mesh
    file: ../meshes/spot/spot_triangulated.obj
    material: cow
    transform: {rotate: {axis: [0, 1, 0], angle: 180}}
