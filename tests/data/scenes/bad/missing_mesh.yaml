objects:
  - name: jar
    mesh: {file: ../meshes/no_such_mesh.stl}
# expect: 3:18: cannot load mesh `/
# expect: 3:18: tests/data/scenes/meshes/no_such_mesh.stl`: 
