# Catalogue sizing (docs/sizing.md "Catalogue sizing"): the lightest of three shipped motor
# datasheets that, one per wheel of the paper's 8x8 (scenarios/paper-datasheet.yaml: the soil
# road, average driver, ambient 40 °C), keeps a mean average speed of at least 30 km/h over 4
# routes of 500 m, at the vehicle's gear ratio 10 and at 16. The datasheets are relative to this
# file; paper-62kw.yaml gives no mass, so it cannot be ordered by mass and is not listed.
scenario: paper-datasheet.yaml
seeds: 1..4
set: { stop.distance_m: 500, route.length_m: 500 }
free:
  - key: vehicle.motor.datasheet
    catalogue:
      - ../motors/uqm-powerphase-100.yaml
      - ../motors/honda-pm49.yaml
      - ../motors/westinghouse-ac75.yaml
    order: mass
  - { key: vehicle.gear.ratio, values: [10, 16] }
targets:
  - { figure: average_speed_kmh, statistic: mean, at_least: 30 }
