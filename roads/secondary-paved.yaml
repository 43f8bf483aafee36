# Secondary paved road: statistics of k(s), grade(s), mu(s), f(s) (docs/model.md §6.2). ENGINEERING
# ESTIMATES from road design norms, not measured statistics: design speed 60–80 km/h, minimum
# radius ~150 m, maximum grade ~6 % (AASHTO Green Book, SP 34.13330 class III–IV roads);
# worn asphalt mu 0.6–0.85, f 0.012–0.02.
name: secondary-paved
description: Two-lane secondary asphalt road, design speed 60–80 km/h.
source: engineering estimates from road design norms (see header); not from the paper.
surface: asphalt
harmonics: 64
curvature:
  sigma_k_per_m: 0.004     # estimate
  min_radius_m: 150        # design norm for 60–70 km/h
  correlation:
    model: exponential_cosine
    correlation_length_m: 150  # estimate
    wavelength_m: 800          # estimate
    cutoff_wavelength_m: 50    # estimate
grade:
  sigma_grade: 0.025       # estimate
  max_abs_grade: 0.06      # design norm: 6 %
  correlation: { model: exponential, correlation_length_m: 250, cutoff_wavelength_m: 50 }  # estimate
friction:
  mu_min: 0.6              # handbook: worn/patched asphalt
  mu_max: 0.85
  marginal: uniform
  correlation: { model: exponential, correlation_length_m: 100, cutoff_wavelength_m: 10 }  # estimate
resistance:
  f_min: 0.012             # handbook
  f_max: 0.02
  marginal: uniform
  correlation: { model: exponential, correlation_length_m: 100, cutoff_wavelength_m: 10 }  # estimate
mu_f_correlation: 0.0      # estimate
