sbl: world-model
version: 2
actions: [FORWARD]
