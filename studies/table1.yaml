# The paper's Table 1 as a study: the authors' three maps with their 100 tasks each, the
# authors' two parameter sets (SR, ST) and our tuned presets (SR+, ST+), straight-line
# reference (the authors' protocol), 5 seeds. The README's comparisons with the authors rest on
# this study's intervals.
name: table1
description: "Table 1 on the authors' maps: SR, ST (the authors' parameters) and SR+, ST+ (tuned), 5 seeds"
seeds: 5
scenarios:
  - scenarios/authors_map_1.yaml
  - scenarios/authors_map_2.yaml
  - scenarios/authors_map_3.yaml
methods:
  SR: authors_sr
  ST: authors_st
  SR+: terranav_sr
  ST+: terranav_st
