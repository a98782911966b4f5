sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
priority: ["%", "~", "z>"]
