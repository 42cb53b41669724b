# Whitted's scene (scenes/whitted.yaml) with physical materials, for the light that eye rays
# cannot find: the glass sphere, here solid and a little lower, focuses each point light into a
# bright spot on the checkerboard (light -> glass -> floor -> eye). Whitted's recursion dims the
# shadow ray through the glass and the path tracer almost never finds a point light through it;
# stochastic progressive photon mapping traces photons from the lights (docs/caustics.md):
#   lucent render scenes/gallery/caustic.yaml -o caustic.png
#   lucent render scenes/gallery/caustic.yaml -o path.png --integrator path --spp 256
# The point lights are physical here (intensity I gives I / r^2), unlike Whitted's.
camera:
  from: [0, 1.2, -1]
  at: [0, -1.2, 10]
  up: [0, 1, 0]
  fov: 37.3
  resolution: [640, 360]

background: [0.024, 0.067, 0.084]   # Whitted's sky, a tenth as bright, so that the spots stand out

render:
  integrator: sppm
  spp: 64                 # iterations
  photons: 400000         # per iteration
  sppm_radius: 0.08
  max_depth: 8

textures:
  - name: checks
    type: checker
    even: [1, 0.05, 0.05]
    odd: [1, 0.9, 0.1]
    size: 1.25

materials:
  - {name: floor, type: diffuse, texture: checks, color: 0.8}
  - {name: mirror, type: conductor, color: [0.75, 0.75, 0.8]}
  - {name: glass, type: dielectric, ior: 1.5}

# Whitted's two lights, brought five times nearer the glass along the same directions, so that
# more of their photons pass through it.
lights:
  - type: point
    position: [4.4, 13.4, 2.4]
    color: 100
  - type: point
    position: [-5.6, 9.3, 8.8]
    color: 100

shapes:
  - type: box
    min: [-5, -3.01, 5.5]
    max: [5, -3, 17]
    material: floor
  - type: sphere
    center: [-1.3, -1.3, 11]
    radius: 1.5
    material: mirror
  - type: sphere
    center: [0.5, -0.7, 8]
    radius: 1.4
    material: glass
