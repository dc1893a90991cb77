fx: 5
fy: 5
cx: 8
cy: -1
