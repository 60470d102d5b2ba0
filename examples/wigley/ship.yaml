# Wigley hull (verification.md §2): y = (B/2)(1 - (2ξ)²)(1 - (ζ/T)²) below the design waterline, wall-sided above.
ship:
  name: Wigley hull
  type: cargo
  subdivision_length_m: 100
  breadth_m: 10
hull:
  wigley: {length_m: 100, breadth_m: 10, draft_m: 6.25, depth_m: 10, stations: 81, waterlines: 41}
loadcases:
  - name: LC            # at the design draft: Δ = ρ·(4/9)·L·B·T = 2847.2 t; KB 3.906 + BMt 1.371 = KM 5.278 m
    displacement_t: 2847.222
    lcg_m: 50
    tcg_m: 0
    vcg_m: 4.5
