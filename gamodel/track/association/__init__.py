"""Association: which detection is which marker in every camera (Ringer & Lasenby 2000, section 4).

May import: gamodel.errors, gamodel.vision, and nothing else of gamodel.track.
"""
