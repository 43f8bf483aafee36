# Off-road track (unpaved forest / field track, with grade): statistics of k(s), grade(s), mu(s),
# f(s) (docs/model.md §6.2). ENGINEERING ESTIMATES, not measured statistics: speeds 15–30 km/h, minimum
# radius ~15 m, grades up to ~30 % (17°); dirt/mud mu 0.2–0.7, f 0.04–0.25 (handbook values for
# soft soil; Wong, Theory of Ground Vehicles, gives this order of magnitude).
name: offroad-track
description: Unpaved off-road track with grades, soft soil and mud patches.
source: engineering estimates (see header); not from the paper.
surface: soil
harmonics: 64
curvature:
  sigma_k_per_m: 0.03      # estimate
  min_radius_m: 15         # estimate: tight turns of a track between trees
  correlation:
    model: exponential_cosine
    correlation_length_m: 50   # estimate
    wavelength_m: 200          # estimate
    cutoff_wavelength_m: 15    # estimate
grade:
  sigma_grade: 0.08        # estimate
  max_abs_grade: 0.30      # estimate: 30 % (about 17°), the steepest a track is driven
  correlation: { model: exponential, correlation_length_m: 120, cutoff_wavelength_m: 20 }  # estimate
friction:
  mu_min: 0.2              # handbook: mud
  mu_max: 0.7              # handbook: dry firm dirt
  marginal: uniform
  correlation: { model: exponential, correlation_length_m: 40, cutoff_wavelength_m: 8 }  # estimate
resistance:
  f_min: 0.04              # handbook: firm dirt
  f_max: 0.25              # handbook: soft soil / mud
  marginal: beta           # estimate: soft patches are rarer than firm ground
  beta_a: 2
  beta_b: 4
  correlation: { model: exponential, correlation_length_m: 40, cutoff_wavelength_m: 8 }  # estimate
mu_f_correlation: -0.5     # estimate (docs/model.md §6.1): wet soil is both slippery and soft
