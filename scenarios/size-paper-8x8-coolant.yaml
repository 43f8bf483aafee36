# Sizing plan (docs/sizing.md, "Worked example"): the smallest coolant flow of the paper's 8x8
# (vehicles/paper-8x8.yaml, 40 l/min as built) at which the 95th percentile, over 20 typical
# 2 km soil routes, of the peak motor-outlet coolant temperature is at most 65 °C. Every
# candidate flow is run on the same 20 routes (common random numbers).
#   iwdsim size scenarios/size-paper-8x8-coolant.yaml -o out-size
scenario: paper-8x8-soil.yaml
seeds: 1..20
free:
  - key: vehicle.cooling.flow_lpm
    min: 5
    max: 60
    tolerance: 0.5
targets:
  - figure: max_motor_outlet_c
    statistic: p95
    at_most: 65
    monotone: decreasing
