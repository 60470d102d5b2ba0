ship:
  name: box barge
  type: cargo
  subdivision_length_m: 100
  breadth_m: 20
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - name: C1
    box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}
    permeability: 0.95
loadcases:
  - name: LC
    displacement_t: 10250
    lcg_m: 50
    tcg_m: 0
    vcg_m: 6
damage_cases:
  - name: D1
    compartments: [C1]
subdivision:
  zones_x_m: [0, 20, 40, 60, 80, 100]
  initial_conditions: {ds: LC, dp: LC, dl: LC}
roll:                 # roll dynamics: radius of gyration and damping ratio
  kxx_m: 7.0
  zeta: 0.05
