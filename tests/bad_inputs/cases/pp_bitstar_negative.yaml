bitstar:
  samples_per_batch: -1
