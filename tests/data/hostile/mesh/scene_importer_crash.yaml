# expect: 31 4:18: assimp's importer
objects:
  - name: m
    mesh: {file: importer_crash.dae}
