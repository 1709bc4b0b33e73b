# Published oblique impacts (docs/diagnose.md, "Kharaz, Gorham & Salman 2001"): data kharaz_oblique.csv
# (source and digitisation in its header), baseline kharaz_oblique.yaml (the published material values).
# Noise: the digitised points' uncertainty, about 1–2 % of each figure's axis range, plus the scatter
# of repeated impacts the paper shows (a few hundredths in v_t'/v_t): 0.02 in the ratio, 1° in the rebound
# angle (axis 0–60°), 15 rad/s in the spin (axis 0–700 rad/s).
kind: oblique_impact
scene: kharaz_oblique.yaml
data: kharaz_oblique.csv
impact_speed_m_s: 3.9
noise: {vt_ratio: 0.02, rebound_angle_deg: 1.0, spin_rad_s: 15.0}
