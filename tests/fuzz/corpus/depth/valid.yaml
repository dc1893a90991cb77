fx: 5.0
fy: 5.0
cx: 3.5
cy: 2.5
