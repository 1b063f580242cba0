name: r
wheels: 4
