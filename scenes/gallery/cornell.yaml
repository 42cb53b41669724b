# The Cornell box of Morgan McGuire's archive (public domain, scenes/cornell) with its own MTL
# materials: Kd colours, and Ke on the light quad, which makes the quad an area light (its two
# triangles are sampled by area). For Whitted's recursion the ambient term stands in for the
# light that bounces between the walls; the path tracer computes that light and ignores ambient:
#   lucent render scenes/gallery/cornell.yaml -o cb.exr --integrator path --spp 256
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
    file: ../cornell/CornellBox-Original.obj
