# On the dense board (2 cm between neighbouring circles): "Pick up the large green circle." — the
# 6 cm disc is lifted, the fingers opened only as wide as its neighbours leave room for and turned
# to the widest gaps; nothing else is touched.
name: token-board-pick-up-large-circle
seed: 401
duration: 25
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}
events:
  - {at: 3.0, say: "Pick up the large green circle."}
expect:
  - {said: "^okay$"}
  - {within: 25, lifted: large_green_circle}
  - {within: 25, touched: [large_green_circle], only: true}
  - {never: {said: "can't"}}
