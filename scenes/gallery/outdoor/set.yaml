# The set for the outdoor scenes (noon.yaml, afternoon.yaml, sunset.yaml): a pale stone ground,
# a clay bunny, spheres of white paint, gold and glass. Units are metres.
materials:
  - {name: ground, type: diffuse, color: [0.45, 0.42, 0.38]}
  - {name: paint, type: principled, color: [0.8, 0.8, 0.78], roughness: 0.4}
  - {name: clay, type: diffuse, color: [0.72, 0.42, 0.3]}
  - {name: gold, type: conductor, metal: gold, roughness: 0.15}
  - {name: glass, type: dielectric, ior: 1.5}
shapes:
  - {type: disk, center: [0, 0, 0], normal: [0, 1, 0], radius: 200, material: ground}
  - {type: sphere, center: [-1.3, 0.5, -0.4], radius: 0.5, material: paint}
  - {type: sphere, center: [1.35, 0.45, -0.2], radius: 0.45, material: gold}
  - {type: sphere, center: [0.45, 0.3, 0.9], radius: 0.3, material: glass}
  - type: mesh
    file: ../../meshes/stanford-bunny.obj
    material: clay
    transform: [{scale: 7}, {translate: [0.05, -0.23, 0.1]}]
