# Whitted's scene as a short animation (docs/animation.md): the camera swings through 50 degrees
# round the spheres while the glass sphere bobs up and down, 24 frames.
#   lucent render scenes/animation/whitted-orbit.yaml -o orbit.####.png
animation:
  frames: [1, 24]
  interpolation: smooth    # Catmull-Rom through the keys: no jolt at frame 12

camera:
  at: [-0.4, -0.6, 9.5]
  up: [0, 1, 0]
  fov: 37.3
  resolution: [320, 180]
  keys:
    - {frame: 1, from: [4.4000, 1.2, 0.1528]}
    - {frame: 12, from: [0.0000, 1.2, -1.0000]}
    - {frame: 24, from: [-4.4750, 1.2, -0.1853]}

background: [0.235294, 0.67451, 0.843137]
ambient: [1, 1, 1]

render:
  max_depth: 8
  min_weight: 0.00390625

textures:
  - name: checks
    type: checker
    even: [1, 0.05, 0.05]
    odd: [1, 0.9, 0.1]
    size: 1.25

materials:
  - name: floor
    texture: checks
    ambient: 0.1
    diffuse: 0.8
  - name: mirror
    color: [0.5, 0.5, 0.55]
    ambient: 0.02
    diffuse: 0.25
    specular: 0.6
    shininess: 100
    reflection: 0.75
  - name: glass            # outer surface of the shell: air outside, glass inside
    color: [1, 1, 1]
    ambient: 0
    diffuse: 0.02
    specular: 0.8
    shininess: 200
    transmission: 0.95
    ior: 1.5
    fresnel: true
  - name: glass-inner      # inner surface: glass outside, air inside, so the ratio inverts
    color: [1, 1, 1]
    ambient: 0
    diffuse: 0.02
    specular: 0.8
    shininess: 200
    transmission: 0.95
    ior: 0.666667
    fresnel: true

lights:
  - type: point
    position: [20, 70, -20]
    color: [0.5, 0.5, 0.5]
  - type: point
    position: [-30, 50, 12]
    color: [0.5, 0.5, 0.5]

shapes:
  - type: box
    min: [-5, -3.01, 5.5]
    max: [5, -3, 17]
    material: floor
  - type: sphere
    center: [-1.3, -1.3, 11]
    radius: 1.5
    material: mirror
  - type: group            # the glass shell, keyed: up 0.6 at frame 12, back down at 24
    transform_keys:
      - {frame: 1, transform: {translate: [0, 0, 0]}}
      - {frame: 12, transform: {translate: [0, 0.6, 0]}}
      - {frame: 24, transform: {translate: [0, 0, 0]}}
    children:
      - type: sphere
        center: [0.5, 0.1, 8]
        radius: 1.4
        material: glass
      - type: sphere
        center: [0.5, 0.1, 8]
        radius: 1.3
        material: glass-inner
