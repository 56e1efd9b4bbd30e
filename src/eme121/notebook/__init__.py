"""What only the notebooks call: publishing recordings and animations (:mod:`.publish`), the
live ipywidgets explorer (:mod:`.widgets`), a chapter's schematic and live explorer by model
id (:mod:`.figures`, :mod:`.explorers`) and its errata (:mod:`.errata`)."""
