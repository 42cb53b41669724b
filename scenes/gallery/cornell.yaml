# The Cornell box of Morgan McGuire's archive (public domain, ../shared/scenes/cornell) with its
# own MTL materials: Kd colours, and Ke on the light quad, which makes the quad an area light
# (its two triangles are sampled by area). The ambient term stands in for the light that would
# bounce between the walls; path tracing would compute it.
camera:
  from: [0, 1, 3.5]
  at: [0, 1, 0]
  fov: 40
  resolution: [400, 400]
ambient: 0.25
render:
  spp: 64
  filter: mitchell
shapes:
  - type: mesh
    file: ../../../shared/scenes/cornell/CornellBox-Original.obj
