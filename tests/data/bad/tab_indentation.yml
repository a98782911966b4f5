sbl: world-model
version: 1
rules:
	- id: "1"
