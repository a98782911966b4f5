kind: settings
acting:
  until: never
