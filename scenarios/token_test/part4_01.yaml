# Token Test Part IV (Section 3): two referents, each with its size: "Touch the small white square
# and the large green circle." — the hand touches exactly those two, in the order said.
name: token-part4-01
seed: 128
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the small white square and the large green circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [small_white_square, large_green_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
