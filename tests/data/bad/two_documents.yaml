sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
---
sbl: world-model
version: 1
