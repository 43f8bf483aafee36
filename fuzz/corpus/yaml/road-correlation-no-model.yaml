name: r
curvature:
  sigma_k_per_m: 0.0008
  min_radius_m: 600
  correlation: { correlation_length_m: 500 }
grade:
  sigma_grade: 0.015
  max_abs_grade: 0.04
  correlation: { model: exponential, correlation_length_m: 100 }
