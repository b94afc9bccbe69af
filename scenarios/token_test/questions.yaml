# Questions answered from the interaction histories (thesis §3.5.2): colour from the colour
# category, weight as told, what was touched from the Tap outcomes, and an affordance
# ("liftable") from the predicted success of the Lift fragment — after the run in which a gray
# battery slipped out of the hand twice (checks/cannot-lift.yaml).
name: token-questions
after: ../checks/cannot-lift.yaml
seed: 11
duration: 40
motivations: [collision, social]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.1, at: [0.42, 0.16]}
    - {id: yellow_ball, shape: sphere, radius: 0.03, color: yellow, mass: 0.05, at: [0.55, 0.02]}
    - {id: battery, shape: box, size: [0.05, 0.05, 0.05], color: gray, mass: 2.5, at: [0.50, -0.12]}
events:
  - {at: 2.0, say: "What color is the ball?"}
  - {at: 4.0, say: "The yellow ball is light."}
  - {at: 6.0, say: "Is the yellow ball heavy?"}
  - {at: 8.0, say: "Is the red block heavy?"}
  - {at: 10.0, say: "What is light?"}
  - {at: 12.0, say: "Is the gray block liftable?"}
  - {at: 14.0, say: "Touch the red block."}
  - {at: 36.0, say: "What did you touch?"}
  - {at: 38.0, say: "What color is the blue block?"}
expect:
  - {within: 4, said: "^the ball is yellow$"}
  - {within: 8, said: "^no, it is light$"}
  - {within: 10, said: "^I don't know$"}
  - {within: 12, said: "^the yellow ball$"}
  - {within: 14, said: "^probably not$"}
  - {said: "^I touched the red block$"}
  - {said: "^I don't see the blue block$"}
  - {never: {said: "can't"}}
