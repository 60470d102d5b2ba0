# Box barge with wing tanks joined by a cross-flooding duct and a door to the hold aft of them: the test
# ship of `floodline flood` (progressive flooding in time) and of the index with cross-flooding.
ship:
  name: cross-flooding barge
  type: cargo
  subdivision_length_m: 100
  breadth_m: 20
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - name: WS
    box: {x_m: [40, 60], y_m: [6, 10], z_m: [0, 10]}
    permeability: 1.0
  - name: WP
    box: {x_m: [40, 60], y_m: [-10, -6], z_m: [0, 10]}
    permeability: 1.0
    air_vented: false   # no air pipe: with `flood --air` its trapped air resists the cross-flooding
  - name: HOLD
    box: {x_m: [20, 40], y_m: [-10, 10], z_m: [0, 10]}
    permeability: 1.0
loadcases:
  - name: LC
    displacement_t: 10250
    lcg_m: 50
    tcg_m: 0
    vcg_m: 6
damage_cases:
  - name: DS
    compartments: [WS]
  - name: DP
    compartments: [WP]
  - name: DSP           # both wing tanks: the static end state of DS after cross-flooding
    compartments: [WS, WP]
flood_openings:
  - name: duct
    kind: cross_flooding
    from: WS
    to: WP
    area_m2: 0.3
    position_m: [50, 0, 0.2]
    loss_coefficients: [0.5, 1.0]   # inlet and outlet: F = 1/√1.5 (MSC.362(92))
  - name: hold door
    kind: door
    from: WS
    to: HOLD
    area_m2: 2.0
    position_m: [40, 8, 0]
    height_m: 2.0
    collapse_head_m: 8.0
subdivision:
  zones_x_m: [0, 20, 40, 60, 80, 100]
  initial_conditions: {ds: LC, dp: LC, dl: LC}
  edition: "2020"
