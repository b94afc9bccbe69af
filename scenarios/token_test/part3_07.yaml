# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# red circle and the yellow square." — the hand touches exactly those two, in the order said.
name: token-part3-07
seed: 126
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the red circle and the yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_circle, large_yellow_square], only: true, in_order: true}
  - {never: {said: "can't"}}
