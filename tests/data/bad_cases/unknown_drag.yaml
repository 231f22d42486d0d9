# expect-key: coupling.drag
coupling:
  preset: custom
  drag: stokes
