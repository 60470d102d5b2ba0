# A small sweep for the command-line tests (tests/cli/study_test.sh).
ship: barge.yaml
parameters:
  - {name: bhd50, transverse_bulkhead: {x_m: 50}, range_m: [42, 58]}
  - {name: wing, longitudinal_bulkhead: {zones: [2, 3], y_m: 7}, range_m: [6, 8]}
sweep: {grid: {bhd50: 3, wing: 2}}
optimise: {minimise: wing, subject_to: [passes], max_evaluations: 8}
