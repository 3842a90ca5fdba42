I0: {min: 300, max: 200}
