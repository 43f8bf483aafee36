# Wet motorway / highway: statistics of the random functions k(s), grade(s), mu(s), f(s)
# (docs/model.md §6.2). ENGINEERING ESTIMATES from road design norms and handbook friction values, not
# measured statistics: design speed 100–120 km/h, minimum radius ~600 m and maximum grade ~4 %
# (AASHTO Green Book, SP 34.13330 class I–II roads); wet asphalt mu 0.4–0.6, f 0.012–0.018.
name: highway-wet
description: Wet asphalt highway, design speed 100–120 km/h.
source: engineering estimates from road design norms (see header); not from the paper.
surface: asphalt
harmonics: 64
curvature:
  sigma_k_per_m: 0.0008    # estimate: long straights and curves of 1–3 km radius
  min_radius_m: 600        # design norm for 120 km/h
  correlation:
    model: exponential_cosine
    correlation_length_m: 500  # estimate
    wavelength_m: 3000         # estimate: one left–right swing per ~3 km
    cutoff_wavelength_m: 200   # estimate: no curvature changes over less than 200 m (transitions)
grade:
  sigma_grade: 0.015       # estimate
  max_abs_grade: 0.04      # design norm: 4 %
  correlation:
    model: exponential
    correlation_length_m: 400  # estimate
    cutoff_wavelength_m: 100   # estimate (vertical curves)
friction:
  mu_min: 0.4              # handbook wet asphalt
  mu_max: 0.6
  marginal: uniform
  correlation: { model: exponential, correlation_length_m: 200, cutoff_wavelength_m: 20 }  # estimate
resistance:
  f_min: 0.012             # handbook: wet asphalt, water film adds resistance
  f_max: 0.018
  marginal: uniform
  correlation: { model: exponential, correlation_length_m: 200, cutoff_wavelength_m: 20 }  # estimate
mu_f_correlation: -0.3     # estimate: deeper water film = less grip, more drag
