# A design study of the example cargo ship (docs/studies.md): the engine-room forward bulkhead, the
# wing-tank bulkheads of holds 5-8 and the tank top.
ship: ship.yaml
parameters:
  - {name: bhd48, transverse_bulkhead: {x_m: 48}, range_m: [44, 52]}
  - {name: wing, longitudinal_bulkhead: {zones: [5, 8], y_m: 10}, range_m: [9, 11]}
  - {name: tanktop, deck: {z_m: 1.5}, range_m: [1.2, 1.8]}
sweep: {grid: {bhd48: 5}}
optimise: {maximise: attained_index, max_evaluations: 20}
