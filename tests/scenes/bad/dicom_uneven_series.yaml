# expect: 8: uneven slice spacing
# The series has a gap: 202.5 mm between two of its slices, the rest 2.5 mm apart.
mgr: 1
nodes:
  ct:
    type: image.volume
    file: ../../../data/dicom/test_files/dicomdirtests/DICOMDIR
    series: Routine Brain
