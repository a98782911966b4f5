sbl: world-model
version: 1
# café in Latin-1
actions: [FORWARD]
