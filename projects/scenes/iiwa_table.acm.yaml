robot: iiwa
pairs: []
