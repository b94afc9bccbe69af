# A fault of the speaker: "the red apple is heavy", then "the red apple is light". The
# newer statement wins (each is a SetX fragment writing the weight); the apple is then picked up.
name: fault-contradictory
seed: 307
duration: 25
motivations: [collision, social]
scene:
  objects:
    - {id: red_apple, shape: apple, radius: 0.03, color: red, mass: 0.2, at: [0.50, -0.12]}
events:
  - {at: 2.0, say: "The red apple is heavy."}
  - {at: 4.0, say: "The red apple is light."}
  - {at: 6.0, say: "Pick up the red apple."}
expect:
  - {within: 24, lifted: red_apple}
  - {belief: red_apple, field: weight, value: light}
  - {never: {said: "can't"}}
