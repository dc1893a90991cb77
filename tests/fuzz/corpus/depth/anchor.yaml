fx: &f 5
fy: *f
cx: 1
cy: 1
? [a, b]
: 1
