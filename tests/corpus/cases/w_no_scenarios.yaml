planners: [simple]
