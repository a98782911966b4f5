# A world file in Latin-1, not UTF-8: the name is café.
kind: world
name: café
