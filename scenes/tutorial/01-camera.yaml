# Step 1 (docs/tutorial.md): the camera and the view plane. One ray from the eye through each
# pixel of a view plane in front of it; with nothing to hit, every ray returns the background.
camera:
  from: [0, 1.6, 6]
  at: [0, 0.7, 0]
  fov: 40
  resolution: [200, 150]
background: [0.25, 0.45, 0.7]
