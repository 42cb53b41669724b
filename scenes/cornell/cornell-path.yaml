# McGuire's Cornell box (public domain; see README.md) for the path tracer: the mesh brings its MTL
# materials (Kd, and Ke on the light quad, which makes the quad an area light). The camera and
# settings are those of the Blender Cycles peer (peers/cycles/cornell.py of the shared data) and of
# bench/pathtracer.sh, which overrides spp, max_depth and threads on the command line.
camera:
  from: [0, 1, 3.5]
  at: [0, 1, 0]
  up: [0, 1, 0]
  fov: 40
  resolution: [512, 512]
render:
  integrator: path
  spp: 64
  filter: box
shapes:
  - type: mesh
    file: CornellBox-Original.obj
