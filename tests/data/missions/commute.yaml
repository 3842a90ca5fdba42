# A user-written mission whose name no template section names: a commute
# mostly at 8-22 m/s on an ISO 8608 class C road, one hour.
name: my commute
speed: {min: 8, max: 22, distribution: beta, a: 2, b: 2}
road: {class: C}
duration: 3600
