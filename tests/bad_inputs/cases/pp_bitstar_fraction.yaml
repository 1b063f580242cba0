bitstar:
  samples_per_batch: 2.5
