# expect-key: coupling.drag
coupling:
  preset: HDF
  drag: sanjeevi
