# The built-in gait (optimization::DefaultGait), as a file to copy and edit.
# Each phase: a relative duration and the fingers holding the lid; the others
# swing to their next contact. At least `min_holding` fingers hold at every
# instant, and every finger must both hold and swing once per cycle.
name: pairs-then-thumb
min_holding: 3
phases:
  - {name: hold all,         duration: 1, contact: [FF, MF, RF, LF, TH]}
  - {name: FF+MF reposition, duration: 1, contact: [RF, LF, TH]}
  - {name: hold all,         duration: 1, contact: [FF, MF, RF, LF, TH]}
  - {name: RF+LF reposition, duration: 1, contact: [FF, MF, TH]}
  - {name: hold all,         duration: 1, contact: [FF, MF, RF, LF, TH]}
  - {name: TH reposition,    duration: 1, contact: [FF, MF, RF, LF]}
