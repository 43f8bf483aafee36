vehicle: ../vehicles/paper-8x8.yaml
route: { file: route.csv }
driver: { type: replay, file: inputs.csv }
stop: { time_s: 2 }
