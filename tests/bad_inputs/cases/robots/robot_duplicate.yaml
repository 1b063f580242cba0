name: r
name: s
