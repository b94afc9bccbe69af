# Token Test Part IV (Section 3): two referents, each with its size: "Touch the large white circle
# and the large yellow square." — the hand touches exactly those two, in the order said.
name: token-part4-04
seed: 161
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the large white circle and the large yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_white_circle, large_yellow_square], only: true, in_order: true}
  - {never: {said: "can't"}}
