# No live view.
type: none
