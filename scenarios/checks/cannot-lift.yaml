# A request the robot cannot carry out (thesis §3.5.2 speech output): "pick up the gray block" —
# the heavy battery slips out of the hand twice, the outcome statistics make a third lift not
# worth trying, and the robot says it can't do that, and why, instead of trying for ever.
name: cannot-lift
seed: 2
duration: 12
motivations: [collision, social]
scene:
  objects:
    - {id: battery, shape: box, size: [0.05, 0.05, 0.05], color: gray, mass: 2.5, at: [0.50, -0.12]}
events:
  - {at: 2.0, say: "pick up the gray block"}
expect:
  - {said: "^okay$"}
  - {within: 11, said: "^I can't do that: it slipped out of the hand$"}
  - {never: {lifted: battery}}
  - {belief: battery, field: weight, value: heavy}
