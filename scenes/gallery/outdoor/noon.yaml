# An outdoor scene under Preetham's daylight sky (docs/photography.md). The sun 65 degrees up, behind the camera on the left: sunny 16 (ISO 100, 1/125 s at f/16).
#   lucent render scenes/gallery/outdoor/noon.yaml -o noon.png
camera:
  from: [0, 0.9, 5.4]
  at: [0, 0.75, 0]
  focal_length: 35      # mm on a 36 mm sensor
  resolution: [480, 270]
  iso: 100
  shutter: 0.008
  f_number: 16
sky: {sun_elevation: 65, sun_azimuth: 140, turbidity: 3}
tonemap: {operator: khronos-neutral}
# The sun reflected by gold and focused by glass onto the ground makes rare, very bright paths:
# clamped at 1e5 cd/m^2 (a sunlit white wall is about 3e4), a small bias for a clean picture.
render: {integrator: path, spp: 64, clamp: 1e5}
include: set.yaml
