# Part II on a sparse board (4 cm between neighbouring circles, 10 cm between their centres): the
# far row stands 0.63 m out, where the small tokens are fewest pixels across.
name: token-board-sparse-part2
seed: 404
duration: 24
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.04}
events:
  - {at: 3.0, say: "Touch the small yellow circle."}
expect:
  - {said: "^okay$"}
  - {within: 24, touched: [small_yellow_circle], only: true}
  - {never: {said: "can't"}}
