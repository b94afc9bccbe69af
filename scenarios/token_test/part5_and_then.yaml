# Token Test Part V (thesis §5.2.1, sequencing): "Touch the blue square and then touch the white
# square." — the blue square first, then the white square, nothing else.
name: token-part5-and-then
seed: 139
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the blue square and then touch the white square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_blue_square, large_white_square], only: true, in_order: true}
  - {never: {said: "can't"}}
