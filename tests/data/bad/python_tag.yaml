sbl: world-model
version: 1
actions: !!python/object/apply:os.system ["echo hacked"]
