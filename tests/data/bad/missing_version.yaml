sbl: world-model
actions: [FORWARD]
rules: []
