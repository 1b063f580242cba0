bitstar:
  samples_per_batch: 4294967295
