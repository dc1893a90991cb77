fx: 5
fx: 6
fy: 5
cx: 1
cy: 1
