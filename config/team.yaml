# Team map sharing and fusion (issue 7; thesis 8.1), the keys of team::teamParameterTable
# (team/include/team/team_parameters.hpp, where each default is explained). Units as the
# thesis' tables use them: mm, ms, mm², mm/s²; rates in Hz, budgets in bytes per second.
# max-teammodel-age and teammate-diameter are mapping keys (table 6.1), not repeated here.

# --- Sharing -------------------------------------------------------------------------------
share-rate: 2.0                    # Hz, shares per second when the budget allows
share-downsampling-factor: 4       # 5 cm map -> 20 cm share cells (37 x 27 on the carpet)
share-max-downsampling-factor: 8   # coarsest factor (40 cm) before the rate is lowered
share-fine-quantisation: false     # false: 11 levels, error <= 0.05; true: 256, error <= 1/255
share-zstd-level: 19               # zstd level; a 1 kB grid compresses in well under 1 ms
bandwidth-budget: 1250             # B/s per robot = 10 kbit/s = 1 % of the 1 Mbit/s rule
share-max-clock-offset: 500        # ms, largest teammate clock offset corrected (else refused)
share-max-clock-skew: 100          # ms a share may be stamped ahead of its sender's est. clock
share-clock-window: 10000          # ms of receiver time the offset is estimated over (20 shares)
share-clock-confirm-shares: 3      # consecutive shares that confirm a teammate's new clock base
share-min-delay: 33.3333333333333  # ms, one frame at 30 Hz: the fastest share's assumed delay

# --- Fusion --------------------------------------------------------------------------------
share-min-reliability: 0.3         # [0;1], senders below this: pose shown, grid not fused
share-evidence-fraction: 0.5       # [0;1], a teammate's log-odds count as f of an own
share-cell-max-probability: 0.95   # a teammate's cell is bounded to [0.05, 0.95]
team-evidence-max-probability: 0.99 # the teammates' summed log-odds are clamped once to it

# --- Team-aware gaze -----------------------------------------------------------------------
team-gaze-weight: 1.0              # entropy of sigma(logit p_own + w g L_team); 0: solo gaze
team-gaze-own-radius: 1000         # mm, own evidence alone within it (front, next 3 s of walk)
team-gaze-own-ramp: 500            # mm over which the team evidence fades in beyond it

# --- Opponents -----------------------------------------------------------------------------
opponent-min-occupancy: 0.7        # [0;1], cells above this are opponent evidence
opponent-min-area: 7500            # mm², three 5 cm cells
opponent-max-area: 500000          # mm², larger clusters are walls, not robots
opponent-explained-margin: 150     # mm around the robot itself and static objects
opponent-measurement-std-dev: 100  # mm, sigma0 of a centroid's noise sigma0 + k d
opponent-measurement-std-dev-per-metre: 50  # mm/m, k of sigma0 + k d
opponent-gate-chi-square: 9.21     # squared Mahalanobis gate, chi-square 2 dof at 99 %
opponent-confirm-hits: 3           # detections in opponent-confirm-frames confirm a track
opponent-confirm-frames: 5         # tracking frames (every opponentTrackingInterval frames)
opponent-delete-misses: 2          # tracking frames in a row seen free in view: deleted
opponent-track-max-age: 2000       # ms without detection before a track is dropped
opponent-merge-distance: 250       # mm, tracks closer than this are merged
opponent-teammate-std-dev: 150     # mm, sigma of a fresh shared teammate pose
opponent-teammate-speed: 250       # mm/s, growth of that sigma with the pose's age
opponent-teammate-max-std-dev: 300 # mm, less certain teammate poses explain nothing
opponent-acceleration-std-dev: 500 # mm/s², white acceleration of the opponent model
opponent-diameter: 400             # mm, footprint of an opponent object

# --- Ball prediction -----------------------------------------------------------------------
ball-acceleration-std-dev: 1000    # mm/s², white acceleration of the ball model

# --- Team ball -----------------------------------------------------------------------------
team-ball-velocity-std-dev: 300    # mm/s, error of a teammate's ball velocity (not shared)
team-ball-gate-probability: 0.99   # chi-square gate: d² > -2 ln(1 - p) = 9.21 is an outlier
team-ball-validity-decay-time: 3000 # ms over which a teammate's ball loses its validity
team-ball-own-min-validity: 0.5    # [0;1], own ball used (and gating) from this validity on
