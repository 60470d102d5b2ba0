# The barge of tests/engine/study_test.cpp: a double bottom, wing tanks in zones 2-3, four zones.
ship:
  name: study barge
  type: cargo
  subdivision_length_m: 100
  breadth_m: 20
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - {name: DB1, type: liquid, box: {x_m: [0, 25], y_m: [-10, 10], z_m: [0, 1.2]}}
  - {name: H1, type: dry_cargo, box: {x_m: [0, 25], y_m: [-10, 10], z_m: [1.2, 10]}}
  - {name: DB2, type: liquid, box: {x_m: [25, 50], y_m: [-10, 10], z_m: [0, 1.2]}}
  - {name: WP2, type: liquid, box: {x_m: [25, 50], y_m: [7, 10], z_m: [1.2, 10]}}
  - {name: WS2, type: liquid, box: {x_m: [25, 50], y_m: [-10, -7], z_m: [1.2, 10]}}
  - {name: H2, type: dry_cargo, box: {x_m: [25, 50], y_m: [-7, 7], z_m: [1.2, 10]}}
  - {name: DB3, type: liquid, box: {x_m: [50, 75], y_m: [-10, 10], z_m: [0, 1.2]}}
  - {name: WP3, type: liquid, box: {x_m: [50, 75], y_m: [7, 10], z_m: [1.2, 10]}}
  - {name: WS3, type: liquid, box: {x_m: [50, 75], y_m: [-10, -7], z_m: [1.2, 10]}}
  - {name: H3, type: dry_cargo, box: {x_m: [50, 75], y_m: [-7, 7], z_m: [1.2, 10]}}
  - {name: H4, type: dry_cargo, box: {x_m: [75, 100], y_m: [-10, 10], z_m: [0, 10]}}
loadcases:
  - {name: DS, displacement_t: 12000, lcg_m: 50, tcg_m: 0, vcg_m: 5.0}
  - name: DP
    displacement_t: 10000
    lcg_m: 50
    tcg_m: 0
    vcg_m: 5.0
    tanks:
      - {name: DB2, fill: 0.5}
      - {name: DB3, volume_m3: 300}
  - {name: DL, displacement_t: 8500, lcg_m: 50, tcg_m: 0, vcg_m: 5.2}
subdivision:
  zones_x_m: [0, 25, 50, 75, 100]
  initial_conditions: {ds: DS, dp: DP, dl: DL}
