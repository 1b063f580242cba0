# 10,000 trials to show that a long study survives being killed (scripts/study_kill_resume.sh
# kills it three times with SIGKILL and checks each resume): the tuned SR+ and ST+ presets on
# the 100 tasks of the procedural pits and ramp maps, straight-line reference, 25 seeds.
# About 0.14 s a trial on an idle core.
name: resume_10k
description: "SR+ and ST+ on the procedural pits and ramp maps, 25 seeds (10,000 trials)"
seeds: 25
scenarios:
  - scenarios/pits.yaml
  - scenarios/ramp.yaml
methods:
  SR+: terranav_sr
  ST+: terranav_st
