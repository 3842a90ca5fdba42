I0: {max: lots}
Q0: {min: .nan}
