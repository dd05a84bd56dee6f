# A rollrisk study as a Kubernetes indexed Job: pod i (JOB_COMPLETION_INDEX, 0-based)
# runs shard i+1 of N into /results/shard_<i+1>, with --resume so that a retried pod
# keeps the cells its shard had finished. N is `completions`, given to rollrisk as
# ROLLRISK_SHARD_COUNT (keep the two equal). When the Job has succeeded, merge the shard
# folders with merge-job.yaml.
#
#   kubectl create configmap rollrisk-study --from-file=study.toml=configs/ropax_polar.toml \
#       --from-file=ropax.toml=configs/ropax.toml --from-file=hulls/ropax_offsets.csv
#   kubectl apply -f deploy/k8s/study-indexed-job.yaml
#   kubectl wait --for=condition=complete job/rollrisk-study --timeout=24h
#   kubectl apply -f deploy/k8s/merge-job.yaml
#
# The study file's `ship` path is resolved against its own folder (/study here), so
# the ship file and its offsets go into the same ConfigMap under the names the study
# and ship files use. The image must hold the rollrisk binary (build it from this
# repository with `cargo build --release`); the PersistentVolumeClaim must be
# ReadWriteMany, shared by every pod and the merge. `$$` is Kubernetes' escape of `$`
# in args (the shell then computes the shard folder).
apiVersion: batch/v1
kind: Job
metadata:
  name: rollrisk-study
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2 # retries per shard (Kubernetes ≥ 1.29; else backoffLimit)
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: rollrisk:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec rollrisk run /study/study.toml --shard auto
              --out /results/shard_$$((JOB_COMPLETION_INDEX + 1))
              --resume --quiet --threads 2
          env:
            - name: ROLLRISK_SHARD_COUNT
              value: "8" # = completions
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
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
