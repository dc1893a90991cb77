fx: 5
  fy: [
