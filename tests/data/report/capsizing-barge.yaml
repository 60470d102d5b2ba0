# A box barge whose damage cases end badly: flooding the port half of the midship compartment capsizes it,
# flooding both wings of the fore end sinks it. The report must say so instead of breaking.
ship:
  name: capsizing barge (report test)
  type: cargo
  subdivision_length_m: 100
  breadth_m: 20
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 6}
compartments:
  - {name: MP, type: void, box: {x_m: [30, 70], y_m: [0, 10], z_m: [0, 6]}}
  - {name: MS, type: void, box: {x_m: [30, 70], y_m: [-10, 0], z_m: [0, 6]}}
  - {name: F, type: void, box: {x_m: [0, 30], y_m: [-10, 10], z_m: [0, 6]}}
  - {name: A, type: void, box: {x_m: [70, 100], y_m: [-10, 10], z_m: [0, 6]}}
loadcases:
  - {name: LC, displacement_t: 8200, lcg_m: 50, tcg_m: 0, vcg_m: 9.5}
damage_cases:
  - {name: HALF, compartments: [MP]}
  - {name: ENDS, compartments: [F, A, MS]}
subdivision:
  zones_x_m: [0, 30, 70, 100]
  initial_conditions: {ds: LC, dp: LC, dl: LC}
roll:
  kxx_m: 7
  zeta: 0.05
