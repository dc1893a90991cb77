fx: -5
fy: 0
cx: 1
cy: 1
