# The reference study's Ro-Ro ship (../../../shared/reference/, Table 2), reconstructed: the hull so far.
# Subdivision (15 zones, the study's tanks), load cases LC1–LC8 and the calibration to Table 5 come next.
ship:
  name: Ro-Ro (reference study, Table 2 hull)
  type: cargo
  subdivision_length_m: 173
  breadth_m: 26
hull:
  parametric:               # fitted on its own mesh to Table 2 at T = 6.5 m
    lpp_m: 173
    breadth_m: 26
    depth_m: 15.7           # to the public spaces deck
    draft_m: 6.5
    cb: 0.561
    cp: 0.604
    cm: 0.929
    cwp: 0.794
    lcb_m: 78.73            # Table 2 gives the LCG; at even keel the LCB lies under it
    km_m: 14.08
loadcases:
  - name: TABLE2            # Table 2's condition: ∇ 16 391 m³, KG 11.04 m, LCG 78.73 m -> GM 3.04 m
    displacement_t: 16800.8
    lcg_m: 78.73
    tcg_m: 0
    vcg_m: 11.04
roll:
  kxx_m: 12.25              # Table 2 roll radius of gyration
  zeta: 0.05
