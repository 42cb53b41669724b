camera: {from: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0], fov: 45, width: 8, height: 8}
background: [0.1, 0.2, 0.3]
render: {max_depth: 4, spp: 2, sampler: sobol, filter: tent}
tonemap: {operator: reinhard, exposure: 0.5}
materials:
  - {name: red, color: [0.8, 0.1, 0.1], diffuse: 0.9, specular: 0.2, shininess: 20}
lights:
  - {type: point, position: [2, 2, 5], color: 1}
shapes:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: red}
  - type: group
    transform: [{translate: [1, 0, 0]}, {rotate: {axis: [0, 1, 0], angle: 30}}, {scale: 2}]
    shapes:
      - {type: plane, point: [0, -1, 0], normal: [0, 1, 0], material: red}
