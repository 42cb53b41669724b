# Physically based materials under one rectangular area light, for the path tracer. Back row,
# left to right: a silver mirror, rough gold (roughness 0.2), polished copper and a principled
# (glTF metallic-roughness) blue paint. Front row: smooth glass, rough glass (roughness 0.3) and
# red plastic with a smooth coat. A faint environment (the background) lights the shadows.
#   lucent render scenes/gallery/materials.yaml -o materials.png
camera:
  from: [0, 3.4, 6.5]
  at: [0, 0.3, -0.3]
  fov: 28
  resolution: [400, 250]

background: [0.08, 0.085, 0.1]   # a uniform environment light in path tracing

render:
  integrator: path
  spp: 64

textures:
  - {name: tiles, type: checker, size: 0.5, even: [0.45, 0.45, 0.43], odd: [0.1, 0.1, 0.1]}

materials:
  - {name: floor, type: diffuse, texture: tiles}
  - {name: backdrop, type: diffuse, color: [0.55, 0.55, 0.6]}
  - {name: silver, type: conductor, metal: silver}
  - {name: gold, type: conductor, metal: gold, roughness: 0.2}
  - {name: copper, type: conductor, metal: copper, roughness: 0.05}
  - {name: paint, type: principled, color: [0.1, 0.25, 0.7], metallic: 0, roughness: 0.35}
  - {name: glass, type: dielectric, ior: 1.5}
  - {name: frosted, type: dielectric, ior: 1.5, roughness: 0.3}
  - {name: plastic, type: plastic, color: [0.7, 0.08, 0.05], ior: 1.5}

lights:
  - type: rect                      # edge_u x edge_v points down: it emits towards the floor
    corner: [-2, 3, -1]
    edge_u: [4, 0, 0]
    edge_v: [0, 0, 2]
    color: 5

shapes:
  - type: polygon                   # floor, facing up
    points: [[-4.5, 0, 3], [4.5, 0, 3], [4.5, 0, -2.5], [-4.5, 0, -2.5]]
    material: floor
  - type: polygon                   # backdrop, facing the camera
    points: [[-4.5, 0, -2.5], [4.5, 0, -2.5], [4.5, 3, -2.5], [-4.5, 3, -2.5]]
    material: backdrop
  - {type: sphere, center: [-2.1, 0.45, -1], radius: 0.45, material: silver}
  - {type: sphere, center: [-0.7, 0.45, -1], radius: 0.45, material: gold}
  - {type: sphere, center: [0.7, 0.45, -1], radius: 0.45, material: copper}
  - {type: sphere, center: [2.1, 0.45, -1], radius: 0.45, material: paint}
  - {type: sphere, center: [-1.4, 0.45, 0.6], radius: 0.45, material: glass}
  - {type: sphere, center: [0, 0.45, 0.6], radius: 0.45, material: frosted}
  - {type: sphere, center: [1.4, 0.45, 0.6], radius: 0.45, material: plastic}
