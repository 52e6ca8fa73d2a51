robot: spot
pairs: []
