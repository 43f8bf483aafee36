# Traffic-compacted soil road: the road of the paper's example run (Kotiev et al., the 8x8 run on
# a 2 km typical route; docs/model.md §6.2). Statistics of the random functions k(s), mu(s), f(s).
# Units are in the key names; every number says where it came from.
name: soil-compacted
description: Traffic-compacted soil (dirt) road, winding, no separate grade.
source: Kotiev et al. (paper) for the mu and f ranges; docs/model.md §6.2 for the curvature statistics.
surface: soil              # OpenDRIVE lane material label
harmonics: 64              # N harmonics per random function; docs/model.md §6.1 (16…64)

curvature:
  # CALIBRATED: sigma_k_per_m is the one number tuned so that the "average" automatic driver on
  # the paper's vehicle reproduces the paper's steady average speed of 34.7 km/h on this road.
  # Calibration (scenarios/paper-8x8-soil.yaml, seeds 1–10, `make validation`), driver with the
  # handling map, per-wheel k_mu and its 25 % lateral reserve:
  #   0.010 → 36.91 km/h, 0.0115 → 34.61 km/h (−0.3 %), 0.012 → 33.91 km/h.
  # 0.0115 is kept: within ±5 % of the paper. It lies below docs/model.md §6.2's quasi-static estimate of
  # 0.02–0.025 because this driver slows for the wheel that works hardest, not for the average
  # wheel, and plans steady turns at 75 % of its k_mu. Std before the radius limit; the realised
  # std after clipping at 1/min_radius_m is printed by `iwdsim route`. Changing the driver or
  # this value invalidates the calibration: redo it (docs/validation.md).
  sigma_k_per_m: 0.0115
  min_radius_m: 30         # docs/model.md §6.2, design norms for 30–40 km/h roads: R_min 30–60 m
  correlation:
    model: exponential_cosine
    correlation_length_m: 80   # docs/model.md §6.2 (the paper gives no curvature statistics)
    wavelength_m: 300          # meander wavelength, docs/model.md §6.2
    cutoff_wavelength_m: 25    # docs/model.md §6.1, §6.2: shorter wavelengths make no sense for a road

friction:                  # maximum tyre–road friction mu_max [-]
  mu_min: 0.31             # paper: mu_s_max = 0.31…0.85 on traffic-compacted soil
  mu_max: 0.85             # paper
  marginal: uniform        # docs/model.md §6.1 default; the paper gives only the range
  correlation:
    model: exponential
    correlation_length_m: 50   # engineering estimate (patches of wet/dry soil); not in the paper
    cutoff_wavelength_m: 10    # engineering estimate: no friction changes over less than ~10 m

resistance:                # rolling (total motion) resistance coefficient f [-]
  f_min: 0.015             # paper: f_sum = 0.015…0.14 (total resistance, grade included)
  f_max: 0.14              # paper
  marginal: uniform        # docs/model.md §6.1 default
  correlation:
    model: exponential
    correlation_length_m: 50   # engineering estimate, as for friction
    cutoff_wavelength_m: 10    # engineering estimate

# The paper gives no correlation of mu and f; 0 keeps to what the paper states.
mu_f_correlation: 0.0
# No grade: the paper's f_sum already includes the grade resistance.
