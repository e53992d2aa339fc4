# expect: 7: 13 DICOM series here; pick one with 'series:'
# A folder of studies holds several series: MGR lists them instead of taking the first.
mgr: 1
nodes:
  ct:
    type: image.volume
    file: ../../../data/dicom/test_files/dicomdirtests
