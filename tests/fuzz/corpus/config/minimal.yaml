data: {sst: {files: x.nc}}
