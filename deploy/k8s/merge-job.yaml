# Merge the shard folders of deploy/k8s/study-indexed-job.yaml (8 shards) into
# /results/merged, once that Job has completed. rollrisk merge refuses shards of another
# study or engine version and a missing or unfinished shard, naming it. The merge reads
# the study and ship files again (at the path the shards ran them from), so the same
# ConfigMap is mounted at /study.
apiVersion: batch/v1
kind: Job
metadata:
  name: rollrisk-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: rollrisk:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec rollrisk merge $$(seq -f /results/shard_%g 1 8) --out /results/merged
          volumeMounts:
            - { name: study, mountPath: /study }
            - { name: results, mountPath: /results }
      volumes:
        - name: study
          configMap:
            name: rollrisk-study
            items:
              - { key: study.toml, path: study.toml }
              - { key: ropax.toml, path: ropax.toml }
              - { key: ropax_offsets.csv, path: hulls/ropax_offsets.csv }
        - name: results
          persistentVolumeClaim:
            claimName: rollrisk-results
