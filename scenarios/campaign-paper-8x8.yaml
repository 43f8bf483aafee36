# The paper's experiment as a campaign (docs/campaigns.md "The shipped plan"): the Table 1 8x8
# on 200 typical 2 km soil roads (seeds 1–200) at three gear ratios and two coolant flows, with
# the average driver at 40 °C ambient. 1200 jobs; on 2 cores about 10 minutes:
#   iwdsim campaign scenarios/campaign-paper-8x8.yaml -o out/campaign-paper-8x8
scenario: paper-8x8-soil.yaml
seeds: 1..200
design:
  grid:
    vehicle.gear.ratio: [8, 10, 12]
    vehicle.cooling.flow_lpm: [20, 40]
