; Spot starts at its dock in room r1 with the chest of drawers c1 (eraser e1
; in its closed top drawer). Door d1, closed, joins r1 to r2, where the board
; b1 hangs on the wall beside the door and the filing cabinet f1 stands.
(define (problem erase-board)
  (:domain spot-erase)
  (:objects dock - dock c1 - chest d1 - door f1 - surface b1 - board e1 - eraser
            r1 r2 - room)
  (:init (at dock) (robot-in r1) (hand-empty)
         (in-room dock r1) (in-room c1 r1) (in-room d1 r1) (in-room d1 r2)
         (in-room f1 r2) (in-room b1 r2)
         (connects d1 r1 r2) (connects d1 r2 r1)
         (opens-from d1 r1) (closes-from d1 r2)
         (in e1 c1))
  (:goal (erased b1)))
