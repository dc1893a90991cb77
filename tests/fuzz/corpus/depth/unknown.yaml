fx: 5
fy: 5
cx: 1
cy: 1
k1: 0.1
