# Light from an HDR environment map (docs/photography.md): Poly Haven's sunset (scenes/hdri),
# importance sampled, turned 120 degrees about +Y, lighting silver, rough copper, glass, plastic
# and paint on a diffuse floor; auto exposure and Khronos PBR Neutral develop it.
#   lucent render scenes/gallery/environment.yaml -o environment.png
camera:
  from: [0, 1.1, 5]
  at: [0, 0.45, 0]
  fov: 32
  resolution: [480, 270]
environment: {file: ../hdri/sunset.exr, rotation: 120}
tonemap: {operator: khronos-neutral, auto_exposure: true}
render: {integrator: path, spp: 64}
materials:
  - {name: floor, type: diffuse, color: 0.4}
  - {name: silver, type: conductor, metal: silver}
  - {name: copper, type: conductor, metal: copper, roughness: 0.2}
  - {name: glass, type: dielectric, ior: 1.5}
  - {name: plastic, type: plastic, color: [0.05, 0.2, 0.6], ior: 1.5}
  - {name: paint, type: principled, color: [0.8, 0.75, 0.7], roughness: 0.5}
shapes:
  - {type: disk, center: [0, 0, 0], normal: [0, 1, 0], radius: 3, material: floor}
  - {type: sphere, center: [-2, 0.4, 0], radius: 0.4, material: silver}
  - {type: sphere, center: [-1, 0.4, 0], radius: 0.4, material: copper}
  - {type: sphere, center: [0, 0.4, 0], radius: 0.4, material: glass}
  - {type: sphere, center: [1, 0.4, 0], radius: 0.4, material: plastic}
  - {type: sphere, center: [2, 0.4, 0], radius: 0.4, material: paint}
