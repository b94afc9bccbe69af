# Thesis §4.9, §5.2.2: "Move the green block to the left of the red block." — a place 15 cm to
# the left of the landmark (the robot's left), made a location schema; the block is carried and
# put down there.
name: token-move-left-of
seed: 9
duration: 40
motivations: [collision, social]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.1, at: [0.40, 0.02]}
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.50, -0.12]}
events:
  - {at: 2.0, say: "Move the green block to the left of the red block."}
expect:
  - {within: 38, lifted: green_block}
  - {relation: [green_block, left_of, red_block]}
  - {moved: red_block, max: 0.03}
