# expect-key: gass
gass:
  density: 1.2
