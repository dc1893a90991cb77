fx: [5]
fy: {a: 1}
cx: .nan
cy: 1e400
