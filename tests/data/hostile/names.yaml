# Every name-bearing field holds markup, gnuplot and shell syntax (#19 items 1-2): the report must show
# them as text, run no command and write no script that could.
ship:
  name: "<script>alert(1)</script> `touch /tmp/floodline-hostile-ship` !x"
  type: cargo
  subdivision_length_m: 100
  breadth_m: 20
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - {name: "C1 <img src=x onerror=alert(2)> ' system(\"touch /tmp/floodline-hostile-c1\")", permeability: 0.95,
     box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}}
  - {name: "C2 `touch /tmp/floodline-hostile-c2` & @x", permeability: 0.95,
     box: {x_m: [60, 80], y_m: [-10, 10], z_m: [0, 10]}}
loadcases:
  - {name: "LC <b>bold</b> '' \" !touch /tmp/floodline-hostile-lc", displacement_t: 10250, lcg_m: 50, tcg_m: 0, vcg_m: 6}
damage_cases:
  - {name: "D1 <script>alert(4)</script>", compartments: ["C1 <img src=x onerror=alert(2)> ' system(\"touch /tmp/floodline-hostile-c1\")"]}
  - {name: "D2 ! `x` <a href=\"javascript:alert(5)\">x</a>", compartments: ["C2 `touch /tmp/floodline-hostile-c2` & @x"]}
subdivision:
  zones_x_m: [0, 20, 40, 60, 80, 100]
  initial_conditions:
    ds: "LC <b>bold</b> '' \" !touch /tmp/floodline-hostile-lc"
    dp: "LC <b>bold</b> '' \" !touch /tmp/floodline-hostile-lc"
    dl: "LC <b>bold</b> '' \" !touch /tmp/floodline-hostile-lc"
roll:
  kxx_m: 7.0
  zeta: 0.05
