# Token Test Part IV (Section 3): two referents, each with its size: "Touch the small green square
# and the large white circle." — the hand touches exactly those two, in the order said.
name: token-part4-03
seed: 130
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the small green square and the large white circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [small_green_square, large_white_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
