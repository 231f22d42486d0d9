# expect-key: (top level)
small_bed
