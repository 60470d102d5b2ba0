# A damage case whose name holds a newline followed by a gnuplot shell escape (#19 item 1): bad input.
ship: {name: barge, type: cargo, subdivision_length_m: 100, breadth_m: 20}
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - {name: C1, permeability: 0.95, box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}}
loadcases:
  - {name: LC, displacement_t: 10250, lcg_m: 50, tcg_m: 0, vcg_m: 6}
damage_cases:
  - {name: "D1\n!touch /tmp/floodline-hostile-newline\n#", compartments: [C1]}
