# One mesh file placed three times (one BVH, three instances): as it is, stretched and
# turned, and scaled down; the lights come from an included file.
camera:
  from: [0, 0.25, 0.45]
  at: [0, 0.1, 0]
  fov: 40
  resolution: [480, 360]
background: [0.1, 0.1, 0.15]
include: two-lights.yaml
materials:
  - name: clay
    color: [0.8, 0.6, 0.5]
    specular: 0.2
    shininess: 40
  - name: floor
    color: [0.6, 0.6, 0.6]
shapes:
  - type: plane
    normal: [0, 1, 0]
    point: [0, 0.033, 0]
    material: floor
  - type: group
    transform: {translate: [0, 0, 0]}
    children:
      - type: mesh
        file: ../meshes/stanford-bunny.obj
        material: clay
      - type: mesh
        file: ../meshes/stanford-bunny.obj
        material: clay
        transform: [{scale: [0.6, 1.3, 0.6]}, {rotate: {axis: [0, 1, 0], angle: 90}}, {translate: [0.14, 0, -0.05]}]
      - type: mesh
        file: ../meshes/stanford-bunny.obj
        material: clay
        transform: [{scale: 0.7}, {euler: [0, -60, 0]}, {translate: [-0.15, 0.01, -0.02]}]
