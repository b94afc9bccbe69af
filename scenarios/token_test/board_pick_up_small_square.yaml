# On the dense board: "Pick up the small white square." — the 3 cm cube among larger neighbours is
# lifted and nothing else is touched.
name: token-board-pick-up-small-square
seed: 402
duration: 25
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}
events:
  - {at: 3.0, say: "Pick up the small white square."}
expect:
  - {said: "^okay$"}
  - {within: 25, lifted: small_white_square}
  - {within: 25, touched: [small_white_square], only: true}
  - {never: {said: "can't"}}
