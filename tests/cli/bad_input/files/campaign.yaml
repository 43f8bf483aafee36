# A campaign plan of one quick job (the corpus's truck, docs/campaigns.md): the plan of the
# campaign cases, whose folders' state files are damaged.
scenario: truck.yaml
seeds: 1
