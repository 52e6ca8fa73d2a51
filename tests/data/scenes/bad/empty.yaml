# nothing but a comment
# expect: 1:1: the scene file is empty; expected a mapping with robots, articulated,
