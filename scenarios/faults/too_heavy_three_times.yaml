# A fault: a 2.5 kg battery the hand cannot lift, asked for three times. The first time
# it slips out of the grip and is believed heavy; the second and third time the outcome statistics
# make lifting it not worth trying: three spoken refusals, no fourth, and it is never lifted.
name: fault-too-heavy-three-times
seed: 306
duration: 40
motivations: [collision, social]
scene:
  objects:
    - {id: battery, shape: box, size: [0.05, 0.05, 0.05], color: gray, mass: 2.5, at: [0.50, -0.12]}
events:
  - {at: 2.0, say: "Pick up the gray block."}
  - {at: 15.0, say: "Pick up the gray block."}
  - {at: 25.0, say: "Pick up the gray block."}
expect:
  - {never: {lifted: battery}}
  - {said: "^I can't do that", min: 3, max: 3}
  - {belief: battery, field: weight, value: heavy}
