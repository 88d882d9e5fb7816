scenarios: {a: 1}
