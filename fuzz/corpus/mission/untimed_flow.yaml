marsupial_ugv:
  poses0: {pose: {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
  poses1: {pose: {position: {x: 1, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0.7071, w: 0.7071}}}
  size: 2
marsupial_uav:
  poses0: {pose: {position: {x: 0, y: 0, z: 1}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
  poses1: {pose: {position: {x: 0.3, y: 1, z: 2}}}
  size: 2
tether:
  length0: {length: 1.5}
  length1: {length: 2.5}
