# Thesis Interaction 5 (§1.1): as the hand closes on a red ball, the ball and a green block are
# swapped. The hand holds the block where vision now sees none of the ball, and sees the ball
# elsewhere: touch and vision disagree, so the grasp is detached from the ball's schema and
# becomes a new object schema's, and the ball's belief location goes back to where vision sees it.
# (The robot then reaches for the ball where it now is; the checks are of the moments after the
# swap.)
name: interaction5-swap
seed: 5
duration: 9
motivations: [collision, curiosity]
scene:
  objects:
    - {id: red_ball, shape: sphere, radius: 0.025, color: red, mass: 0.05, at: [0.50, 0.02]}
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.42, -0.12]}
events:
  - {when: {active: CloseHand}, swap: [red_ball, green_block]}
expect:
  - {within: 8, schemas: [3, 3]}
  - {within: 8, belief: red_ball, field: color, value: red, max: 0.03}
  - {within: 8, touched: [green_block], only: true}
