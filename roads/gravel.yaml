# Gravel road: statistics of k(s), grade(s), mu(s), f(s) (docs/model.md §6.2). ENGINEERING ESTIMATES from
# road design norms, not measured statistics: design speed 40–60 km/h, minimum radius ~60 m,
# maximum grade ~8 % (low-volume road norms); loose/compacted gravel mu 0.4–0.7, f 0.02–0.05.
name: gravel
description: Compacted gravel road, design speed 40–60 km/h.
source: engineering estimates from road design norms and handbook friction tables; not from the paper.
surface: gravel
harmonics: 64
curvature:
  sigma_k_per_m: 0.01      # estimate
  min_radius_m: 60         # design norm for 40–50 km/h
  correlation:
    model: exponential_cosine
    correlation_length_m: 100  # estimate
    wavelength_m: 400          # estimate
    cutoff_wavelength_m: 30    # estimate
grade:
  sigma_grade: 0.03        # estimate
  max_abs_grade: 0.08      # low-volume road norm: 8 %
  correlation: { model: exponential, correlation_length_m: 200, cutoff_wavelength_m: 40 }  # estimate
friction:
  mu_min: 0.4              # handbook: loose to compacted gravel
  mu_max: 0.7
  marginal: uniform
  correlation: { model: exponential, correlation_length_m: 60, cutoff_wavelength_m: 10 }  # estimate
resistance:
  f_min: 0.02              # handbook: compacted to loose gravel
  f_max: 0.05
  marginal: uniform
  correlation: { model: exponential, correlation_length_m: 60, cutoff_wavelength_m: 10 }  # estimate
mu_f_correlation: -0.3     # estimate: loose gravel gives less grip and more resistance
