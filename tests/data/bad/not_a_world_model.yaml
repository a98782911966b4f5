sbl: world
version: 1
name: box
