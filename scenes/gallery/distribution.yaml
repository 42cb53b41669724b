# Distribution ray tracing (Cook, Porter and Carpenter 1984) in one picture: a rectangular area
# light and a soft point light cast penumbrae; a glossy floor blurs its reflections; a frosted
# glass ball; a thin lens focused on the middle ball; and a ball moving while the shutter is open.
camera:
  from: [0, 1.6, 6]
  at: [0, 0.7, 0]
  fov: 32
  resolution: [640, 400]
  aperture: 0.06          # lens radius
  focus_distance: 6.1     # the middle ball is sharp; the front and back ones blur
  shutter: [0, 1]

background: [0.05, 0.06, 0.08]
ambient: 0.15

render:
  spp: 64
  filter: gaussian

materials:
  - name: floor
    color: [0.8, 0.8, 0.78]
    ambient: 0.1
    diffuse: 0.7
    reflection: 0.25
    roughness: 0.15
  - name: red
    color: [0.8, 0.12, 0.1]
    ambient: 0.1
    diffuse: 0.8
    specular: 0.3
    shininess: 60
  - name: frosted
    color: 1
    ambient: 0
    diffuse: 0.05
    transmission: 0.9
    transmission_roughness: 0.12
    ior: 1.5
    fresnel: true
  - name: gold
    color: [0.9, 0.7, 0.3]
    ambient: 0.05
    diffuse: 0.3
    reflection: [0.7, 0.55, 0.3]
    roughness: 0.25
  - name: blue
    color: [0.15, 0.3, 0.8]
    ambient: 0.1
    diffuse: 0.8

lights:
  - type: rect               # a 2 x 1 panel above the scene, facing down
    corner: [-1, 3.5, -1.5]
    edge_u: [2, 0, 0]
    edge_v: [0, 0, 1]
    color: 3
  - type: point              # a soft point light: a sphere of radius 0.3 without falloff
    position: [4, 5, 4]
    radius: 0.3
    color: 0.35

shapes:
  - type: plane
    normal: [0, 1, 0]
    offset: 0
    material: floor
  - type: sphere             # behind the plane of focus: blurred by the lens
    center: [-1.6, 0.7, -2.2]
    radius: 0.7
    material: gold
  - type: sphere             # in focus
    center: [0, 0.7, 0]
    radius: 0.7
    material: frosted
  - type: sphere             # moving right during the shutter
    center: [1.5, 0.45, 1.2]
    radius: 0.45
    material: red
    transform_end: {translate: [0.5, 0, 0]}
  - type: sphere             # in front of the plane of focus
    center: [-0.9, 0.35, 2.6]
    radius: 0.35
    material: blue
