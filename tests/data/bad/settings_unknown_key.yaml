kind: settings
planner:
  budgt: 600
